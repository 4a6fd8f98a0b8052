// Tests for physics/hexapod.cpp: the ODE robot's kinematics agree with the controller's leg
// model, servos track, and foot contacts are sensed.
#include <cmath>

#include <gtest/gtest.h>

#include "core/cpg/leg_kinematics.h"
#include "lab/registry/experiment_spec.h"
#include "lab/runners/walking_experiments.h"

using namespace hexafly;

TEST(Hexapod, FeetFollowTheLegModelOfThePrimitives) {
    // Without gravity the body floats; the feet, in the body frame, must sit where the
    // controller's kinematic model puts them for the commanded angles.
    SimulationConfig c = defaultSimulationConfig();
    c.world.gravity = 0;
    Simulation s(c, 1);
    for (int i = 0; i < 50; ++i)
        s.step();
    double worst = 0;
    for (int k = 0; k < 30; ++k) {
        s.step();
        const SimSnapshot& n = s.snapshot();
        const Pose inv = n.body.inverse();
        for (LegId leg : kAllLegs) {
            const int j = legIndex(leg);
            const Eigen::Vector3d ode = inv.rot * n.footPosition[j] + inv.xyz;
            LegAngles a;  // from the measured joint angles, controller convention
            a.psi = n.jointAngleDeg[3 * j];
            a.alphaF = n.jointAngleDeg[3 * j + 1] + kCoxaLinkElevationDeg;
            a.kappa = -n.jointAngleDeg[3 * j + 2];
            const LegGeometry g = defaultLegGeometry(legType(leg));
            Eigen::Vector3d model = footPosition(g, a, isLeftLeg(leg));
            model.z() -= g.baseHeight + 0.35;  // model: height above ground; robot: coxa bases 0.35 mm below the origin
            worst = std::max(worst, (ode - model).norm());
        }
    }
    EXPECT_LT(worst, 5e-3) << "mm (joint constraint slack at dt = 10 ms; a wrong sign or offset gives ~1 mm)";
}

TEST(Hexapod, ServosTrackTheirTargets) {
    SimulationConfig c = defaultSimulationConfig();
    Simulation s(c, 2);
    double worst = 0, sum = 0;
    int n = 0;
    for (int i = 0; i < 600; ++i) {
        s.step();
        if (i < 100)
            continue;
        for (int ch = 0; ch < kJointChannels; ++ch) {
            const double e = std::fabs(s.snapshot().jointAngleDeg[ch] - s.snapshot().jointTargetDeg[ch]);
            worst = std::max(worst, e);
            sum += e;
            ++n;
        }
    }
    EXPECT_LT(sum / n, 1.0) << "mean tracking error, deg";
    EXPECT_LT(worst, 6.0) << "worst tracking error, deg";
}

TEST(Hexapod, ServoDampingSoftensTheChosenJointsOnly) {
    // Soft servos (stiffness 60/s x 1000 = 6e4 nN*mm/rad) sag under the robot's weight and
    // adhesion; physics.servo_compliant_joints=femur_tibia keeps the coxa an ideal servo.
    auto meanError = [](ServoParams::Compliant which, int joint) {
        SimulationConfig c = defaultSimulationConfig();
        c.world.servo.damping = 1000;
        c.world.servo.compliant = which;
        Simulation s(c, 2);
        double sum = 0;
        int n = 0;
        for (int i = 0; i < 400; ++i) {
            s.step();
            for (int ch = joint; i >= 100 && ch < kJointChannels; ch += 3, ++n)
                sum += std::fabs(s.snapshot().jointAngleDeg[ch] - s.snapshot().jointTargetDeg[ch]);
        }
        return sum / n;
    };
    const double coxaAll = meanError(ServoParams::Compliant::All, 0);
    const double coxaStiff = meanError(ServoParams::Compliant::FemurTibia, 0);
    const double femurSoft = meanError(ServoParams::Compliant::FemurTibia, 1);
    EXPECT_LT(coxaStiff, 0.5 * coxaAll) << "deg: the coxa is stiff unless every joint is soft";
    EXPECT_GT(femurSoft, 1.0) << "deg: the soft femur sags";
}

TEST(Hexapod, DroppedRobotSensesContactAndComesToRest) {
    // Legs frozen (a 1000 s stepping period), robot dropped from 1 mm above the floor: no foot
    // contact while it falls (t = sqrt(2 h / g) = 14.3 ms), contact from the landing on, then rest.
    SimulationConfig c = defaultSimulationConfig();
    c.controller.stepPeriodS = 1000;
    c.world.dt = 0.001;
    c.world.adhesion.enabled = false;
    c.dropHeight = 1.0;
    Simulation s(c, 3);
    int firstContactStep = -1;
    for (int i = 1; i <= 1500; ++i) {
        s.step();
        const auto& contact = s.snapshot().footContact;
        if (firstContactStep < 0 && std::count(contact.begin(), contact.end(), true) > 0)
            firstContactStep = i;
    }
    ASSERT_GT(firstContactStep, 0);
    EXPECT_NEAR(firstContactStep * c.world.dt, std::sqrt(2 * 1.0 / c.world.gravity), 0.002) << "s of free fall";
    const auto& contact = s.snapshot().footContact;
    EXPECT_GE(std::count(contact.begin(), contact.end(), true), 3) << "stands on at least three feet";
    EXPECT_LT(s.snapshot().bodyVelocity.norm(), 0.05) << "mm/s at rest";
    EXPECT_TRUE(s.snapshot().upright);
    EXPECT_LT(s.snapshot().body.xyz.z(), 1.0) << "came down";
}
