#pragma once
/// Colours for scalar values on points.

#include <Eigen/Core>
#include <vector>

#include "autoscan/render/scene.h"

namespace autoscan::render {

/// Blue (0) -> cyan -> green -> yellow -> red (1); t is clamped to [0, 1].
Eigen::Vector3f Colormap(float t);

/// Points coloured by `values` mapped from [lo, hi] onto Colormap; values outside are clamped and
/// a non-finite value draws grey. Throws RenderInputError unless there is one value per point.
PointItem ColorByValue(const std::vector<Eigen::Vector3f>& points, const std::vector<float>& values,
                       float lo, float hi, float size_px = 2.0f);

}  // namespace autoscan::render
