#pragma once
// Writing a RegionSet: a machine-readable JSON file and a PNG top view.
//
// JSON (regions.json; the versioned schema: docs/schema/regions.schema.json):
//   {"format": "baseplan.regions", "format_version": 1, "scenario": name, "status": "ok"|..., "message": "",
//    "grid": {"origin_x", "origin_y", "step", "nx", "ny"},      // BaseGrid, Map frame [m]
//    "encoding": "rle",   // run lengths over the row-major cells (index = iy * nx + ix),
//    alternating
//                         // runs of 0s and 1s, starting with a (possibly empty) run of 0s
//    "trays":   [{"id", "yaw", "targets": [object ids], "cells", "area_m2", "rle": [...]}],
//    "objects": [{"tray", "id", "cells", "area_m2", "rle": [...]}],
//    "counts": {...}, "seconds", "threads"}
//
// PNG top view: Map x to the right, Map y up; `pixels_per_cell` pixels per cell; each tray's region
// filled in its own colour (blended where regions overlap), each tray's outline drawn in that
// colour and its id written next to it.

#include <string>
#include <vector>

#include "baseplan/region/region_builder.h"

namespace baseplan::region {

/// Run-length encoding of a mask (see above) and its inverse. decodeRle throws InputError when the
/// runs do not add up to `size`.
std::vector<int> encodeRle(const RegionMask& mask);
RegionMask decodeRle(const std::vector<int>& runs, int size);

/// The JSON document above, as text.
std::string regionsJson(const RegionSet& regions, const std::string& scenario_name);
/// Writes regionsJson to `path`. Throws InputError when the file cannot be written.
void writeRegionsJson(const std::string& path, const RegionSet& regions,
                      const std::string& scenario_name);

struct RegionImageOptions {
  int pixels_per_cell = 3;
  /// Draw one tray's objects instead of the tray regions: the grey level of a cell is the fraction
  /// of that tray's objects graspable from it; -1: all trays' regions.
  int object_tray = -1;
  std::string validate() const;
};

/// Writes the PNG top view. Throws InputError when the file cannot be written.
/// `trays`: the problem's trays (RegionProblem::trays), for their outlines and ids.
void writeRegionsPng(const std::string& path, const RegionSet& regions,
                     const std::vector<TrayTask>& trays, const RegionImageOptions& options = {});

}  // namespace baseplan::region
