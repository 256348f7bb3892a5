#include "autoscan/render/colormap.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "autoscan/render/render_errors.h"

namespace autoscan::render {

Eigen::Vector3f Colormap(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  const float r = std::clamp(2.0f * t - 0.5f, 0.0f, 1.0f);
  const float g = std::max(1.0f - std::abs(2.0f * t - 1.0f), 0.2f);
  const float b = std::clamp(1.5f - 2.0f * t, 0.0f, 1.0f);
  return {r, g, b};
}

PointItem ColorByValue(const std::vector<Eigen::Vector3f>& points, const std::vector<float>& values,
                       float lo, float hi, float size_px) {
  if (values.size() != points.size()) {
    throw RenderInputError(std::to_string(points.size()) + " points but " +
                           std::to_string(values.size()) + " values; give one value per point");
  }
  PointItem item;
  item.size_px = size_px;
  item.positions = points;
  item.colors.reserve(points.size());
  const float span = hi > lo ? hi - lo : 1.0f;
  for (const float v : values) {
    item.colors.push_back(std::isfinite(v) ? Colormap((v - lo) / span)
                                           : Eigen::Vector3f(0.5f, 0.5f, 0.5f));
  }
  return item;
}

}  // namespace autoscan::render
