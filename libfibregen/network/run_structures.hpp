#pragma once
// The structures of an ibsolve results folder as its run.json lists them
// (docs/results-format.md): which network each is, where its points sit in the frames and
// how the scene placed it. Read by ibpost (to find a network's points in the frames) and by
// ibsolve (`"static": {"start_from": ...}`, a start mapped from an earlier run).

#include "network/network.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <vector>

namespace fg {

struct RunStructure {
  std::filesystem::path network;  // as run.json names it (absolute since 2026-12-17)
  Index first = 0, count = 0;     // its points are columns first .. first + count - 1 of a frame
  // X_frame = rotation X_network + translate; identity when run.json predates 2026-12-20,
  // which did not record it (placement_known false).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();
  bool placement_known = false;
};

struct RunStructures {
  Index total_points = 0;  // of every frame
  std::vector<RunStructure> list;
};

// Reads RUN_JSON's "structures" and "points". Throws InputError naming the file and the
// entry when it is not JSON, or an entry lacks a network path, a point range inside
// "points", or has a placement of the wrong shape.
RunStructures read_run_structures(const std::filesystem::path& run_json);

}  // namespace fg
