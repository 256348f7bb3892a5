#pragma once
// Small rasters written by the tests through GDAL: a GeoTIFF elevation model and a grey PNG.

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace autoscan::test {

struct RasterOptions {
  bool georeferenced = true;
  int epsg = 32633;  // UTM zone 33N: metres; 4326 gives degrees
  std::array<double, 6> geotransform = {500000.0, 2.0, 0.0, 4500000.0, 0.0, -2.0};
  bool has_nodata = false;
  double nodata = -9999.0;
};

// Writes `values` (row-major, row 0 on top) as a one-band raster: GTiff with Float32 cells, or
// PNG with Byte cells (through an in-memory copy: GDAL's PNG driver only copies).
inline void WriteRaster(const std::string& path, const std::string& driver, int cols, int rows,
                        const std::vector<double>& values, const RasterOptions& o = {}) {
  GDALAllRegister();
  const bool png = driver == "PNG";
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  GDALDataset* d = mem->Create("", cols, rows, 1, png ? GDT_Byte : GDT_Float32, nullptr);
  std::vector<double> cells = values;
  if (d->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, cols, rows, cells.data(), cols, rows,
                                    GDT_Float64, 0, 0) != CE_None) {
    throw std::runtime_error("cannot write the test raster " + path);
  }
  if (o.has_nodata) d->GetRasterBand(1)->SetNoDataValue(o.nodata);
  if (o.georeferenced) {
    std::array<double, 6> gt = o.geotransform;
    d->SetGeoTransform(gt.data());
    OGRSpatialReference srs;
    srs.importFromEPSG(o.epsg);
    d->SetSpatialRef(&srs);
  }
  GDALDataset* out = GetGDALDriverManager()
                         ->GetDriverByName(driver.c_str())
                         ->CreateCopy(path.c_str(), d, false, nullptr, nullptr, nullptr);
  GDALClose(out);
  GDALClose(d);
}

}  // namespace autoscan::test
