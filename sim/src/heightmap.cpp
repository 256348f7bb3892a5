#include "autoscan/sim/heightmap.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <sstream>

#include "autoscan/sim/errors.h"

namespace autoscan::sim {
namespace {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

Dataset OpenRaster(const std::string& path) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path + ": heightmap file not found (check terrain.heightmap.file)");
  }
  CPLPushErrorHandler(CPLQuietErrorHandler);  // GDAL's own messages go into the one error line
  Dataset d(static_cast<GDALDataset*>(GDALOpen(path.c_str(), GA_ReadOnly)));
  const std::string why = CPLGetLastErrorMsg();
  CPLPopErrorHandler();
  if (!d || d->GetRasterCount() < 1) {
    throw InputError(path + ": cannot read as a raster" + (why.empty() ? "" : " (" + why + ")") +
                     "; give a GeoTIFF elevation model or a grey PNG image");
  }
  return d;
}

// Cell size [m] along x and y from the georeferencing; fails for rotated or angular ones.
Eigen::Vector2d GeoreferencedCell(GDALDataset& d, const std::string& path) {
  double gt[6];
  if (d.GetGeoTransform(gt) != CE_None) {
    throw InputError(path +
                     ": the raster has no georeferencing; give terrain.heightmap.size: [x, y] "
                     "(metres) and, for an image, height_range: [low, high]");
  }
  if (gt[2] != 0.0 || gt[4] != 0.0) {
    throw InputError(path +
                     ": the raster's georeferencing is rotated; warp it north-up first "
                     "(gdalwarp) or give terrain.heightmap.size");
  }
  double metres_per_unit = 1.0;
  if (const OGRSpatialReference* srs = d.GetSpatialRef()) {
    if (srs->IsGeographic()) {
      throw InputError(path +
                       ": the raster is in degrees (a geographic coordinate system); "
                       "reproject it to a metric one, e.g. gdalwarp -t_srs EPSG:<UTM zone>");
    }
    metres_per_unit = srs->GetLinearUnits(static_cast<const char**>(nullptr));
  }
  return {std::abs(gt[1]) * metres_per_unit, std::abs(gt[5]) * metres_per_unit};
}

// Metres per raster value from the band's unit ("m" or none; feet are converted).
double VerticalUnit(GDALRasterBand& band, const std::string& path) {
  std::string unit = band.GetUnitType() ? band.GetUnitType() : "";
  std::transform(unit.begin(), unit.end(), unit.begin(), ::tolower);
  if (unit.empty() || unit == "m" || unit == "metre" || unit == "meter" || unit == "metres" ||
      unit == "meters") {
    return 1.0;
  }
  if (unit == "ft" || unit == "foot" || unit == "feet") return 0.3048;
  if (unit == "us-ft" || unit == "us survey foot") return 1200.0 / 3937.0;
  throw InputError(path + ": height unit '" + unit +
                   "' is not metres or feet; convert the heights to metres");
}

// Full-scale value of an image's data type: heights map 0..full onto height_range.
double FullScale(GDALDataType type, const std::string& path) {
  switch (type) {
    case GDT_Byte:
      return 255.0;
    case GDT_UInt16:
      return 65535.0;
    default:
      throw InputError(path + ": height_range is for 8- or 16-bit grey images; this raster holds " +
                       GDALGetDataTypeName(type) + " values, taken as metres: drop height_range");
  }
}

}  // namespace

HeightGrid LoadHeightmap(const HeightmapSpec& spec) {
  const std::string& path = spec.file;
  Dataset d = OpenRaster(path);
  const int cols = d->GetRasterXSize();
  const int rows = d->GetRasterYSize();
  if (cols < 2 || rows < 2) {
    throw InputError(path + ": the raster has " + std::to_string(cols) + " x " +
                     std::to_string(rows) + " cells; a heightmap needs at least 2 x 2");
  }
  if (static_cast<double>(cols) * rows > 2.5e7) {
    throw InputError(path + ": " + std::to_string(cols) + " x " + std::to_string(rows) +
                     " cells is over 25 million; resample it (gdal_translate -outsize)");
  }
  GDALRasterBand& band = *d->GetRasterBand(1);
  std::vector<double> values(static_cast<std::size_t>(cols) * rows);
  if (band.RasterIO(GF_Read, 0, 0, cols, rows, values.data(), cols, rows, GDT_Float64, 0, 0) !=
      CE_None) {
    throw InputError(path + ": cannot read the raster's cells: " + CPLGetLastErrorMsg());
  }
  int has_nodata = 0;
  const double nodata = band.GetNoDataValue(&has_nodata);
  const auto missing = std::count_if(values.begin(), values.end(), [&](double v) {
    return !std::isfinite(v) || (has_nodata && v == nodata);
  });
  if (missing > 0) {
    throw InputError(path + ": " + std::to_string(missing) +
                     " cells hold no height (NoData); crop them away (gdal_translate -projwin) "
                     "or fill them (gdal_fillnodata.py)");
  }
  double scale = 1.0, offset = 0.0;
  if (spec.height_range) {
    const double full = FullScale(band.GetRasterDataType(), path);
    scale = ((*spec.height_range)[1] - (*spec.height_range)[0]) / full;
    offset = (*spec.height_range)[0];
  } else {
    double gt[6];
    if (d->GetGeoTransform(gt) != CE_None) {
      throw InputError(path +
                       ": the raster has no georeferencing, so its values are not known "
                       "to be metres; give terrain.heightmap.height_range: [low, high] "
                       "(the heights of black and white) and size: [x, y]");
    }
    const double unit = VerticalUnit(band, path);
    scale = band.GetScale() * unit;
    offset = band.GetOffset() * unit;
  }
  Eigen::Vector2d extent;
  if (spec.size) {
    extent = *spec.size;
  } else {
    const Eigen::Vector2d cell = GeoreferencedCell(*d, path);
    extent = {cell.x() * (cols - 1), cell.y() * (rows - 1)};
  }
  HeightGrid g;
  g.nx = cols;
  g.ny = rows;
  g.dx = extent.x() / (cols - 1);
  g.dy = extent.y() / (rows - 1);
  g.x0 = spec.position.x() - 0.5 * extent.x();
  g.y0 = spec.position.y() - 0.5 * extent.y();
  g.heights.resize(values.size());
  for (int r = 0; r < rows; ++r) {
    const int j = rows - 1 - r;  // the top row is +y
    for (int i = 0; i < cols; ++i) {
      g.heights[static_cast<std::size_t>(j) * cols + i] =
          offset + scale * values[static_cast<std::size_t>(r) * cols + i];
    }
  }
  // An image's heights are as its range says; a DEM's lowest node goes to position.z.
  const double low =
      spec.height_range ? 0.0 : *std::min_element(g.heights.begin(), g.heights.end());
  for (double& h : g.heights) h = h - low + spec.position.z();
  return g;
}

HeightGrid RefineGrid(const HeightGrid& grid, double max_spacing) {
  const int k = std::max(1, static_cast<int>(std::ceil(std::max(grid.dx, grid.dy) / max_spacing)));
  if (k == 1) return grid;
  HeightGrid fine;
  fine.nx = (grid.nx - 1) * k + 1;
  fine.ny = (grid.ny - 1) * k + 1;
  fine.x0 = grid.x0;
  fine.y0 = grid.y0;
  fine.dx = grid.dx / k;
  fine.dy = grid.dy / k;
  fine.heights.resize(static_cast<std::size_t>(fine.nx) * fine.ny);
  for (int j = 0; j < fine.ny; ++j) {
    const int cj = std::min(j / k, grid.ny - 2);
    const double sy = static_cast<double>(j - cj * k) / k;
    for (int i = 0; i < fine.nx; ++i) {
      const int ci = std::min(i / k, grid.nx - 2);
      const double sx = static_cast<double>(i - ci * k) / k;
      const double a = grid.At(ci, cj) * (1 - sx) + grid.At(ci + 1, cj) * sx;
      const double b = grid.At(ci, cj + 1) * (1 - sx) + grid.At(ci + 1, cj + 1) * sx;
      fine.heights[static_cast<std::size_t>(j) * fine.nx + i] = a * (1 - sy) + b * sy;
    }
  }
  return fine;
}

TriangleMesh GridMesh(const HeightGrid& grid) {
  TriangleMesh mesh;
  mesh.vertices.reserve(grid.heights.size());
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      mesh.vertices.emplace_back(i * grid.dx + grid.x0, j * grid.dy + grid.y0, grid.At(i, j));
    }
  }
  mesh.triangles.reserve(static_cast<std::size_t>(grid.nx - 1) * (grid.ny - 1) * 2);
  for (int j = 0; j + 1 < grid.ny; ++j) {
    for (int i = 0; i + 1 < grid.nx; ++i) {
      const auto a = static_cast<std::uint32_t>(j * grid.nx + i);
      const auto b = a + 1;
      const auto c = a + static_cast<std::uint32_t>(grid.nx);
      const auto e = c + 1;
      mesh.triangles.push_back({a, b, e});
      mesh.triangles.push_back({a, e, c});
    }
  }
  return mesh;
}

}  // namespace autoscan::sim
