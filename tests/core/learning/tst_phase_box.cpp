// Tests for core/learning/phase_box.cpp: membership, confinement and reflection on the circle
// of phases, wrap-around ranges, and the validation messages.
#include <gtest/gtest.h>

#include "core/learning/phase_box.h"

using namespace hexafly;

TEST(PhaseRange, ContainsConfinesAndReflects) {
    const PhaseRange r{225, 345};
    EXPECT_TRUE(r.contains(225));
    EXPECT_TRUE(r.contains(300));
    EXPECT_TRUE(r.contains(345));
    EXPECT_FALSE(r.contains(350));
    EXPECT_FALSE(r.contains(10));
    EXPECT_DOUBLE_EQ(r.confine(300), 300);
    EXPECT_DOUBLE_EQ(r.confine(355), 345) << "past hi by 10: stops at hi";
    EXPECT_DOUBLE_EQ(r.confine(215), 225) << "past lo by 10: stops at lo";
    EXPECT_DOUBLE_EQ(r.confine(360 + 300), 300);
    EXPECT_DOUBLE_EQ(r.reflect(355), 335) << "10 past hi lands 10 inside";
    EXPECT_DOUBLE_EQ(r.reflect(215), 235);
    EXPECT_DOUBLE_EQ(r.reflect(5), 325) << "20 past hi (through 360)";
    EXPECT_DOUBLE_EQ(r.reflect(100), 230) << "115 past hi (nearer than 125 past lo) lands 115 inside";
    EXPECT_DOUBLE_EQ(PhaseRange({100, 130}).reflect(200), 100) << "the overshoot is capped at the width";
}

TEST(PhaseRange, WrapsThroughZero) {
    const PhaseRange r{330, 390};  // [330, 360) and [0, 30]
    EXPECT_TRUE(r.contains(345));
    EXPECT_TRUE(r.contains(10));
    EXPECT_FALSE(r.contains(40));
    EXPECT_DOUBLE_EQ(r.reflect(40), 20);
    EXPECT_DOUBLE_EQ(r.reflect(320), 340);
    EXPECT_DOUBLE_EQ(r.confine(40), 30);
}

TEST(PhaseBox, ActsOnBothPhasesOnlyWhenEnabled) {
    PhaseBox box;
    box.phi2 = {225, 345};
    box.phi3 = {135, 285};
    EXPECT_TRUE(box.contains({0, 0})) << "a disabled box contains everything";
    EXPECT_DOUBLE_EQ(box.reflect({0, 0}).phi2, 0);
    box.enabled = true;
    EXPECT_FALSE(box.contains({240, 120}));
    const PhasePair r = box.reflect({240, 120});
    EXPECT_DOUBLE_EQ(r.phi2, 240);
    EXPECT_DOUBLE_EQ(r.phi3, 150);
    EXPECT_TRUE(box.contains(r));
    const PhasePair c = box.confine({240, 120});
    EXPECT_DOUBLE_EQ(c.phi3, 135);
}

TEST(PhaseBox, ValidationNamesTheRange) {
    PhaseBox box;
    box.enabled = true;
    box.phi2 = {225, 345};
    box.phi3 = {300, 200};
    try {
        validatePhaseBox(box);
        FAIL() << "hi < lo accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("phi3"), std::string::npos) << e.what();
    }
    box.phi3 = {0, 360};
    EXPECT_THROW(validatePhaseBox(box), std::invalid_argument) << "a full circle is no box";
    box.phi3 = {-10, 50};
    EXPECT_THROW(validatePhaseBox(box), std::invalid_argument);
    box.phi3 = {135, 285};
    EXPECT_NO_THROW(validatePhaseBox(box));
    box.enabled = false;
    box.phi3 = {1, 0};
    EXPECT_NO_THROW(validatePhaseBox(box)) << "a disabled box is not checked";
}
