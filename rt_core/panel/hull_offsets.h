// Hull offsets: the input of the ship-hull mesher, plain data (header only), so that the config loader can fill it
// without linking the panel solver. Seakeeping frame: x forward of midship, heights above the base line.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace shipsim::panel {

// Hull offsets: sections across the ship, as in a ShipX .mgf or a table of offsets.
struct HullOffsets {
  struct Section {
    double x_m = 0;                        // + forward of midship (Lpp/2)
    std::vector<Eigen::Vector2d> points;   // (half-breadth y, height above base z), in order along the girth, from
                                           // the top down or from the centreline up
    int id = 0;                            // the section's number in its source (for messages); 0: none
  };
  std::string name;
  double lpp_m = 0;
  std::vector<Section> sections;           // any order; sorted by x by the mesher
};

}  // namespace shipsim::panel
