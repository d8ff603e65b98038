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
#include <filesystem>
#include <string>
#include <vector>

#include "sim/errors.h"

namespace ontogeny::sim {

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
};

// Reads and checks one object file. Throws ModelError whose message starts with
// "object file 'PATH': " and names the problem: unreadable, MuJoCo rejects it (MuJoCo's message),
// not exactly one top-level body, a body not named like the file, joints in it, no mass, an
// unnamed geom, or unsupported top-level elements.
ObjectModel load_object_file(const std::filesystem::path& file);

// Every *.xml file directly in `dir`, sorted by name (objects.extra_dir). Throws ModelError if
// `dir` is not a readable directory.
std::vector<std::filesystem::path> list_object_files(const std::filesystem::path& dir);

// models_dir() / "objects": the repository's mugs and novel objects.
std::filesystem::path objects_dir();

}  // namespace ontogeny::sim
