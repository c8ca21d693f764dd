#pragma once
// The scene's "flow" block and its flow probes (docs/scene-format.md, "## flow"), parsed
// into flow/flow_spec.hpp's structs. Hooked into scene.cpp: the flow block is read before
// the probes, and a probe whose type is a flow probe type goes to parse_flow_probe.

#include "flow/flow_spec.hpp"
#include "scene/json_reader.hpp"

#include <nlohmann/json_fwd.hpp>

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ib {

// box: the fluid box [m] (the tube must fit in it); base: the scene file's folder.
FlowSpec parse_flow(JsonReader r, const std::filesystem::path& base, const Eigen::Vector3d& box);

// True when the probe's "type" is one of "pressure_drop", "flow_rate", "orifice_area",
// "displacement" (reads nothing from r).
bool is_flow_probe(const JsonReader& r);

// Parses a flow probe; its name must be new to `names` (and is added). pressure_drop,
// flow_rate and orifice_area need the flow block; displacement needs structure <
// num_structures.
FlowProbeSpec parse_flow_probe(JsonReader r, const std::optional<FlowSpec>& flow,
                               std::size_t num_structures, std::set<std::string>& names);

// The resolved flow block / probe entries (for run.json; parse_flow of it gives it back).
nlohmann::json flow_to_json(const FlowSpec& flow);
nlohmann::json flow_probe_to_json(const FlowProbeSpec& probe);

const char* to_string(WallTreatment w);
const char* to_string(FlowProbeType t);

}  // namespace ib
