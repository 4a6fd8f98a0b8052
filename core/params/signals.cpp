#include "core/params/signals.h"

#include <stdexcept>

#include "core/cpg/legs.h"

namespace hexafly {

const std::vector<SignalInfo>& signalRegistry() {
    static const std::vector<SignalInfo> s{
        {"t", "s", "simulated time"},
        {"gait", "", "gait preset of the row (gaits.csv)"},
        {"x", "mm", "body (thorax) position, world x"},
        {"y", "mm", "body position, world y"},
        {"z", "mm", "body height"},
        {"heading_deg", "deg", "body heading (yaw), counter-clockwise from +x"},
        {"roll_deg", "deg", "body roll"},
        {"pitch_deg", "deg", "body pitch"},
        {"upright", "0/1", "body z axis within 60 deg of vertical"},
        {"phi2", "deg", "lag of L2 behind L1 imposed on the command network"},
        {"phi3", "deg", "lag of L3 behind L1 imposed on the command network"},
        {"v_ref", "BL/s", "reference speed"},
        {"seeds", "", "seeds that measured a landscape point"},
        {"upright_seeds", "", "of those, the seeds whose robot stayed upright"},
        {"speed_mean_bl_s", "BL/s", "a landscape point's speed, mean over its upright seeds"},
        {"speed_sd_bl_s", "BL/s", "a landscape point's speed, standard deviation over its upright seeds"},
        {"reflex", "", "avoidance reflex: 0 walking, +1 turning left, -1 turning right, 2 backing up"},
        {"com_x", "mm", "whole robot's centre of mass, world x"},
        {"com_y", "mm", "whole robot's centre of mass, world y"},
        {"stability_margin_mm", "mm",
         "distance from the centre of mass's ground projection to the support polygon's edge (< 0: outside)"},
        {"LEG.contact", "0/1", "foot touches the ground"},
        {"LEG.foot_x", "mm", "foot position in the body frame, forward"},
        {"LEG.foot_y", "mm", "foot position in the body frame, left"},
        {"LEG.foot_z", "mm", "foot position in the body frame, up"},
        {"LEG.stance_cmd", "0/1", "leg commanded in stance"},
        {"LEG.coxa", "deg", "coxa joint angle (robot runs) or command (cpg)"},
        {"LEG.femur", "deg", "femur joint angle or command"},
        {"LEG.tibia", "deg", "tibia joint angle or command"},
        {"CELL.x1", "", "state x1 of a command cell (B1-B3 backbone, L1-R3 legs)"},
        {"CELL.x2", "", "state x2 of a command cell"},
        {"iteration", "", "learning iteration (one settle + measure window)"},
        {"speed_bl_s", "BL/s", "speed over a measuring window (body lengths per second)"},
        {"error", "BL/s", "speed error e = v - v_ref"},
        {"reward", "(BL/s)^2", "reward R = -e^2"},
        {"drf", "(BL/s)^2", "reward change since the last valid window"},
        {"winner", "", "Motor Map neuron whose action led to the window"},
        {"dphi2", "deg", "phase increment of phi2 applied"},
        {"dphi3", "deg", "phase increment of phi3 applied"},
        {"improved", "0/1", "the map moved its weights"},
    };
    return s;
}

namespace {
// "L1.contact" -> "LEG.contact", "B2.x1" -> "CELL.x1"; others unchanged.
std::string patternOf(const std::string& column) {
    const auto dot = column.find('.');
    if (dot == std::string::npos)
        return column;
    const std::string head = column.substr(0, dot), tail = column.substr(dot);
    for (LegId leg : kAllLegs)
        if (head == legName(leg))
            return (tail == ".x1" || tail == ".x2" ? "CELL" : "LEG") + tail;
    if (head == "B1" || head == "B2" || head == "B3")
        return "CELL" + tail;
    return column;
}
}  // namespace

const SignalInfo* findSignal(const std::string& column) {
    const std::string p = patternOf(column);
    for (const SignalInfo& s : signalRegistry())
        if (s.name == p)
            return &s;
    return nullptr;
}

CsvColumns& CsvColumns::add(const std::string& column) {
    if (!findSignal(column))
        throw std::logic_error("CSV column '" + column + "' is not a registered signal (core/params/signals.cpp)");
    m_names.push_back(column);
    return *this;
}

CsvColumns& CsvColumns::perLeg(const std::string& pattern) {
    const auto dot = pattern.find('.');
    for (LegId leg : kAllLegs)
        add(legName(leg) + pattern.substr(dot));
    return *this;
}

std::string CsvColumns::header() const {
    std::string h;
    for (const std::string& n : m_names)
        h += (h.empty() ? "" : ",") + n;
    return h + "\n";
}

}  // namespace hexafly
