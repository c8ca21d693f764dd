#pragma once
// elements.csv: one row per element of one frame, columns exactly
//   element,region,area,principal_green_strain,principal_stretch,principal_eng_strain,
//   fibre1_strain,fibre2_strain,fibre1_piola,fibre2_piola,fold_angle_deg,
//   reference_fold_angle_deg
// (region by name; SI units, angles in degrees; numbers in the shortest form that reads back
// bit for bit). The fold angles (fold_angle.hpp) are last, so the older columns keep their
// places.

#include "post/element_fields.hpp"

#include <filesystem>

namespace fg {

inline constexpr const char* elements_csv_header =
    "element,region,area,principal_green_strain,principal_stretch,principal_eng_strain,"
    "fibre1_strain,fibre2_strain,fibre1_piola,fibre2_piola,fold_angle_deg,"
    "reference_fold_angle_deg";

// Writes atomically (temporary file + rename). Throws std::runtime_error on I/O failure.
void write_elements_csv(const std::filesystem::path& file, const PostModel& model,
                        const ElementFields& fields);

}  // namespace fg
