#pragma once
// Files written the way third-party model libraries write them, made by the tests themselves:
// Collada documents that are Z-up, in another unit and with node transforms (as Gazebo-style
// model libraries ship them).

#include <Eigen/Core>
#include <cstdio>
#include <sstream>
#include <string>

#include "autoscan/sim/mesh.h"

namespace autoscan::test {

/// A Collada 1.4.1 document holding `mesh` (coordinates in the document's unit) under one node
/// whose transform elements are `node_transform` (e.g. "<translate>1 0 0</translate>"), with
/// `<unit meter="unit_metres">` and `<up_axis>Z_UP</up_axis>`.
inline std::string ColladaDocument(const sim::TriangleMesh& mesh, double unit_metres,
                                   const std::string& node_transform) {
  std::ostringstream positions, indices;
  positions.precision(17);
  for (const Eigen::Vector3d& v : mesh.vertices)
    positions << v.x() << ' ' << v.y() << ' ' << v.z() << ' ';
  for (const auto& t : mesh.triangles) indices << t[0] << ' ' << t[1] << ' ' << t[2] << ' ';
  std::ostringstream doc;
  doc << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="unit" meter=")"
      << unit_metres << R"("/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="part-mesh" name="part"><mesh>
      <source id="part-positions">
        <float_array id="part-positions-array" count=")"
      << 3 * mesh.vertices.size() << "\">" << positions.str() << R"(</float_array>
        <technique_common><accessor source="#part-positions-array" count=")"
      << mesh.vertices.size() << R"(" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="part-vertices"><input semantic="POSITION" source="#part-positions"/></vertices>
      <triangles count=")"
      << mesh.triangles.size()
      << R"("><input semantic="VERTEX" source="#part-vertices" offset="0"/><p>)" << indices.str()
      << R"(</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="scene" name="scene">
    <node id="part" name="part">)"
      << node_transform << R"(<instance_geometry url="#part-mesh"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  return doc.str();
}

}  // namespace autoscan::test
