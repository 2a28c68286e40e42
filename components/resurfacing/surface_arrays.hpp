// Per-facet arrays in VTK XML PolyData files: the study adds its maps to a surface.vtp the
// dynamics stage wrote (or to its own copy of the shape), and reads the pooled facets back.
#pragma once

#include <string>
#include <vector>

namespace tidesurf {

struct CellArray {
  std::string name;
  std::vector<double> values;  ///< one per cell (facet)
};

/// Write `out` as `base` (a .vtp) with these cell arrays added, or replaced where a cell array
/// of the name exists (base == out is fine: written atomically). Throws RunError naming the
/// file when base is unreadable or an array's length is not the cell count.
void write_with_cell_arrays(const std::string& base, const std::string& out, const std::vector<CellArray>& arrays);

/// The named cell arrays of a .vtp (first component of each). Throws RunError naming the file
/// and the array when one is missing.
std::vector<std::vector<double>> read_cell_arrays(const std::string& path, const std::vector<std::string>& names);

}  // namespace tidesurf
