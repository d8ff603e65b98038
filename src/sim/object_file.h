#pragma once
// Object files (paper 003's mugs and novel objects): one MJCF file per object, spliced into a
// platform model with a free joint.
//
// The format: a <mujoco> whose <worldbody> holds exactly one <body>, named like the file (mug.xml
// holds <body name="mug">), with geoms and no joints (the loader adds the free joint). Angles are
// degrees (the platform's compiler). The body frame sits at the centre of the object's base, so
// that placing the body at the table top's height sets it on the table. Geoms whose names start
// with "handle" mark the true graspable part; they are for scoring only (a learner never sees
// names). In a platform the object's geoms default to the platform's "object" class (density
// 500 kg/m^3, as a hollow ceramic mug; WorldProbe::subtree_mass gives the mass). Other top-level
// elements (<asset>, <default>, ...) are not supported: a geom chooses its colour with rgba.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/errors.h"

namespace ontogeny::sim {

// What an object file may describe: something a hand can grasp, that sits on the table. The
// masses are those MuJoCo computes for the file alone (default density 1000 kg/m^3, twice the
// platform's), so the bounds are loose on purpose; they refuse a typo (1000 m, 1e6 kg), not an
// unusual object.
inline constexpr double kMinObjectSize = 0.005;       // m, largest extent of the bounding box
inline constexpr double kMaxObjectSize = 1.0;         // m
inline constexpr double kMinObjectMass = 1e-3;        // kg
inline constexpr double kMaxObjectMass = 50.0;        // kg
inline constexpr double kBasePlaneTolerance = 1e-3;   // m that geometry may reach below z = 0
inline constexpr std::uintmax_t kMaxObjectFileBytes = 1 << 20;

struct ObjectModel {
  std::string name;  // the body's name, the file's stem
  std::filesystem::path file;
  // The <body> element as it goes into a platform: the top body without pose attributes, every
  // nested name prefixed with "NAME/" (so that objects never clash with each other or the
  // platform), childclass "object" unless it sets its own. The platform adds pose and free joint.
  std::string body_xml;
  std::vector<std::string> geoms;         // every geom's model name, in file order
  std::vector<std::string> handle_geoms;  // those whose own name starts with "handle"
  bool has_handle() const { return !handle_geoms.empty(); }
  // Axis-aligned bounding boxes in the body frame, metres: of every geom, and of the handle
  // geoms (equal to the whole when there are none). Where an experimenter holds the object out.
  Eigen::Vector3d bounds_lo = Eigen::Vector3d::Zero(), bounds_hi = Eigen::Vector3d::Zero();
  Eigen::Vector3d handle_lo = Eigen::Vector3d::Zero(), handle_hi = Eigen::Vector3d::Zero();
};

// Reads and checks one object file. Throws ModelError whose message starts with
// "object file 'PATH': " and names the problem: unreadable, empty or too large, MuJoCo rejects it
// (MuJoCo's message), not exactly one top-level body, a body not named like the file, joints in
// it, a number that is not finite, an implausible size or mass, geometry below the base plane, no
// geom the camera can see, a geom type other than sphere/capsule/cylinder/box/ellipsoid, an
// unnamed geom, or unsupported top-level elements.
ObjectModel load_object_file(const std::filesystem::path& file);
// The same checks for an object file's text already in memory; `file` names it (its stem is the
// body's name) in messages.
ObjectModel parse_object_file(const std::string& text, const std::filesystem::path& file);

// Every *.xml file directly in `dir`, sorted by name (objects.extra_dir). Throws ModelError if
// `dir` is not a readable directory.
std::vector<std::filesystem::path> list_object_files(const std::filesystem::path& dir);

// models_dir() / "objects": the repository's mugs and novel objects.
std::filesystem::path objects_dir();

}  // namespace ontogeny::sim
