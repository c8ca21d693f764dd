#pragma once
// elements.csv: one row per element of one frame, columns exactly
//   element,region,area,principal_green_strain,principal_stretch,principal_eng_strain,
//   fibre1_strain,fibre2_strain,fibre1_piola,fibre2_piola
// (region by name; SI units; numbers in the shortest form that reads back bit for bit).

#include "post/element_fields.hpp"

#include <filesystem>

namespace fg {

inline constexpr const char* elements_csv_header =
    "element,region,area,principal_green_strain,principal_stretch,principal_eng_strain,"
    "fibre1_strain,fibre2_strain,fibre1_piola,fibre2_piola";

// Writes atomically (temporary file + rename). Throws std::runtime_error on I/O failure.
void write_elements_csv(const std::filesystem::path& file, const Network& network,
                        const ElementFields& fields);

}  // namespace fg
