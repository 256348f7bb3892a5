#pragma once
// The contour-parallel offsets of a known drivable area (Clipper) that the Fermat spiral walks,
// as a tree: each offset level's connected regions, each the child of the region one level out
// that holds it.

#include <vector>

#include "autoscan/planner/fermat_spiral.h"
#include "closed_polyline.h"

namespace autoscan::planner {

/// One connected region of an offset level, walked as one closed contour: its outer edge with
/// each hole spliced in where it comes nearest (around the hole and back: a keyhole).
struct OffsetContour {
  ClosedPolyline ring;
  double depth = 0.0;  // its distance inside the area's edge [m]
  int parent = -1;     // the contour one level out that holds it; -1: none
  std::vector<int> children;
};

/// The contours at depths margin + k x w (k = 0, 1, ...) while any is left (holes of the area
/// smaller than (w / 4)^2 filled first: driven round, not spiralled round), and pockets: where a
/// contour's region holds ground deeper than w / 2 inside it that is also more than w / 2 from
/// its children (the middle of a region narrower than 2 w), the pocket's own contour at w / 2
/// inside it, as one more child. Parents come before their children. `levels` gets the number
/// of levels k with a contour.
std::vector<OffsetContour> OffsetContours(const DrivableRaster& area, double margin, double w,
                                          int& levels);

}  // namespace autoscan::planner
