# Source of meshes/valley.obj, the terrain mesh of valley.yaml. Regenerate with
#   autoscan mesh terrain worlds/sources/valley_terrain.yaml --out worlds/meshes/valley.obj
name: valley_terrain
terrain:
  heightfield: {size: [60, 60], resolution: 1.0, relief: 3.0, feature_size: 25.0, slope_deg: 3.0, seed: 11}
