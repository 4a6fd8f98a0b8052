// Tests for core/learning/avoidance_reflex.cpp (SPEC §3.6).
#include <gtest/gtest.h>

#include "core/learning/avoidance_reflex.h"

using namespace hexafly;

TEST(AvoidanceReflex, TurnsTowardsTheFreerSideForAtLeastTwoCycles) {
    AvoidanceReflex r(AvoidanceParams{});
    EXPECT_EQ(r.update(0.0, 10, 10, 10), 0);
    EXPECT_EQ(r.update(0.1, 8, 3.0, 2.0), +1) << "left is freer: turn left";
    EXPECT_EQ(r.events(), 1);
    EXPECT_EQ(r.update(1.0, 10, 10, 10), +1) << "clear, but not yet for a cycle, nor 2 cycles of turning";
    EXPECT_EQ(r.update(2.6, 10, 10, 10), +1) << "clear 1.6 s but turning only 2.5 s < 3 s";
    EXPECT_EQ(r.update(3.2, 10, 10, 10), 0) << "turned >= 3 s and clear >= 1.5 s";
    EXPECT_EQ(r.update(4.0, 1.0, 2.0, 9.0), -1) << "right is freer";
    EXPECT_EQ(r.events(), 2);
}

TEST(AvoidanceReflex, ObstacleAgainRestartsTheClearTime) {
    AvoidanceReflex r(AvoidanceParams{});
    r.update(0.0, 9, 3, 2);
    r.update(2.0, 9, 9, 9);
    r.update(3.0, 9, 3, 9);  // seen again
    EXPECT_EQ(r.update(3.4, 9, 9, 9), +1);
    EXPECT_EQ(r.update(4.8, 9, 9, 9), +1);
    EXPECT_EQ(r.update(5.0, 9, 9, 9), 0);
    EXPECT_EQ(r.events(), 1);
    AvoidanceParams off;
    off.enabled = false;
    AvoidanceReflex none(off);
    EXPECT_EQ(none.update(0, 0, 0, 0), 0);
}

TEST(AvoidanceReflex, AWedgedTurnTurnsTheOtherWay) {
    AvoidanceReflex r(AvoidanceParams{});  // stuck after 6 cycles (9 s); by default no backing up
    EXPECT_EQ(r.update(0.0, 3, 2, 1), +1);
    EXPECT_EQ(r.update(8.9, 3, 2, 1), +1);
    EXPECT_EQ(r.update(9.0, 3, 2, 1), -1) << "blocked for 6 cycles: the other way";
    EXPECT_EQ(r.escapes(), 1);
    EXPECT_EQ(r.update(17.9, 3, 2, 1), -1);
    EXPECT_EQ(r.update(18.0, 3, 2, 1), +1) << "blocked 6 cycles again";
    EXPECT_EQ(r.escapes(), 2);
    EXPECT_EQ(r.events(), 1);
    r.cancel();
    EXPECT_EQ(r.update(18.1, 9, 9, 9), 0) << "cancelled: walks on";
}

TEST(AvoidanceReflex, AWedgedTurnCanBackUpFirst) {
    AvoidanceParams p;
    p.backUpCycles = 2.0;  // back up 2 cycles (3 s), then turn the other way
    AvoidanceReflex r(p);
    EXPECT_EQ(r.update(0.0, 3, 2, 1), +1);
    for (double t = 0.5; t < 9.0; t += 0.5)
        ASSERT_EQ(r.update(t, 3, 2, 1), +1) << "still blocked at " << t << " s, still turning";
    EXPECT_EQ(r.update(9.0, 3, 2, 1), AvoidanceReflex::kBackUp) << "blocked for 6 cycles: back up";
    EXPECT_EQ(r.escapes(), 1);
    EXPECT_EQ(r.update(11.9, 3, 2, 1), AvoidanceReflex::kBackUp);
    EXPECT_EQ(r.update(12.0, 3, 2, 1), -1) << "after 2 cycles backing: the other side";
    EXPECT_EQ(r.events(), 1) << "one obstacle encounter";
    EXPECT_EQ(r.update(13.0, 9, 9, 9), -1);
    EXPECT_EQ(r.update(15.0, 9, 9, 9), 0) << "turned 2 cycles, clear 1 cycle: walk on";
}

TEST(AvoidanceReflex, ATurnThatClearsInTimeNeverBacksUp) {
    AvoidanceReflex r(AvoidanceParams{});
    r.update(0.0, 3, 2, 1);
    EXPECT_EQ(r.update(8.0, 9, 9, 9), +1);
    EXPECT_EQ(r.update(9.5, 9, 9, 9), 0);
    EXPECT_EQ(r.escapes(), 0);
}
