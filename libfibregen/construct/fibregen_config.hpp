#pragma once
// The fibregen config (docs/fibregen.md), parsed once into typed structs:
//   { "unit": "mm", "mesh_size": 0.5,
//     "surfaces": { "anterior": {"E": 5.4e6, "thickness": 1.0e-4, "bending": 1}, "*": {...} },
//     "chords":   { "chord_*": {"E": 3.0e8, "area": 4.0e-7} },
//     "tethers":  { "annulus": {"stiffness": 1.0e4}, "papillary_*": {"stiffness": 1.0e5} } }
// `unit` is the mesh's length unit; mesh_size is in that unit; material values are SI.
// Keys of surfaces/chords/tethers are physical-group names or globs (`*`, `?`).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace fg {

enum class LengthUnit { m, cm, mm, um };

double metres_per_unit(LengthUnit unit);
const char* unit_name(LengthUnit unit);

// The rest shape of a region's bending beams (issue 8): `initial` = the meshed shape is
// stress-free in bending; `flat` = straight fibres at rest (a leaflet cut from a flat sheet).
enum class BendingRest { initial, flat };

const char* bending_rest_name(BendingRest rest);

struct SurfaceRule {
  std::string pattern;   // group name or glob
  std::string material;  // material name written to the network (default: the pattern)
  double E = 0.0;          // Young's modulus [Pa]
  double thickness = 0.0;  // [m]
  // Bending stiffness beyond the paper (issue 8): a factor on the plate bending modulus
  // D = E h^3 / 12 [N m]; 0 = no bending beams (the paper's model).
  double bending = 0.0;
  BendingRest bending_rest = BendingRest::initial;
};

struct ChordRule {
  std::string pattern;
  double E = 0.0;     // [Pa]
  double area = 0.0;  // cross-section A_c [m^2]
};

struct TetherRule {
  std::string pattern;
  double stiffness = 0.0;  // [N/m]
  // "clamp": a built-in edge for the bending beams (issue 8): where the group's points are
  // boundary edge midpoints of a region with bending, the fibre line is continued straight to
  // a tethered point outside the surface, so the leaflet's slope there is held instead of
  // hinged (construct/beam_network.cpp, add_clamp_beams).
  bool clamp = false;
};

struct FibregenConfig {
  std::string file;  // where it came from, for messages
  LengthUnit unit = LengthUnit::m;
  double mesh_size = 0.0;  // in `unit`; 0 = unset (a .geo keeps its own sizes)
  std::vector<SurfaceRule> surfaces;  // in file order
  std::vector<ChordRule> chords;
  std::vector<TetherRule> tethers;
};

// Throws InputError naming the file and the key on unknown keys, wrong types, missing or
// non-positive values.
FibregenConfig read_fibregen_config(const std::filesystem::path& file);
FibregenConfig parse_fibregen_config(const std::string& json_text, const std::string& where);

// The config with every default filled in, as JSON text (recorded in the network's source).
std::string resolved_config_json(const FibregenConfig& config);

// Glob match: `*` any run of characters (also none), `?` one character.
bool glob_match(std::string_view pattern, std::string_view name);
bool is_glob(std::string_view pattern);

}  // namespace fg
