# PCL as two targets: autoscan_pcl_io (pcl_io, pcl_io_ply, pcl_common: PCD and PLY files, for
# sim/src/pcl_files.cpp) and autoscan_pcl_registration (GICP, NDT, the voxel filter: LiDAR
# odometry, for trial/src/scan_registration.cpp).
#
# Found by hand rather than with find_package(PCL): Debian's PCLConfig.cmake loads VTK's whole
# CMake package for the io component (a few seconds of every configure, and it fails outright
# in a project without the C language because VTK's MPI target needs it) and hands VTK's
# libraries to every target that links PCL. autoscan needs a few PCL libraries and their headers.
find_path(AUTOSCAN_PCL_INCLUDE_DIR pcl/io/pcd_io.h PATH_SUFFIXES pcl-1.13 pcl-1.14 pcl-1.15
          DOC "PCL's headers (Debian: libpcl-dev)")
find_library(AUTOSCAN_PCL_IO_LIBRARY pcl_io)
find_library(AUTOSCAN_PCL_IO_PLY_LIBRARY pcl_io_ply)
find_library(AUTOSCAN_PCL_COMMON_LIBRARY pcl_common)
if(NOT AUTOSCAN_PCL_INCLUDE_DIR OR NOT AUTOSCAN_PCL_IO_LIBRARY OR NOT AUTOSCAN_PCL_IO_PLY_LIBRARY
   OR NOT AUTOSCAN_PCL_COMMON_LIBRARY)
  message(FATAL_ERROR "PCL's I/O (pcl_io, pcl_common and headers) not found: install libpcl-dev "
                      "(bash tools/setup.sh does)")
endif()
add_library(autoscan_pcl_io INTERFACE IMPORTED)
target_include_directories(autoscan_pcl_io SYSTEM INTERFACE "${AUTOSCAN_PCL_INCLUDE_DIR}")
target_link_libraries(autoscan_pcl_io INTERFACE "${AUTOSCAN_PCL_IO_LIBRARY}"
                      "${AUTOSCAN_PCL_IO_PLY_LIBRARY}" "${AUTOSCAN_PCL_COMMON_LIBRARY}")

set(AUTOSCAN_PCL_REGISTRATION_LIBRARIES)
foreach(lib pcl_registration pcl_filters pcl_search pcl_kdtree pcl_sample_consensus pcl_features)
  find_library(AUTOSCAN_PCL_${lib} ${lib})
  if(NOT AUTOSCAN_PCL_${lib})
    message(FATAL_ERROR "PCL's ${lib} not found: install libpcl-dev (bash tools/setup.sh does)")
  endif()
  list(APPEND AUTOSCAN_PCL_REGISTRATION_LIBRARIES "${AUTOSCAN_PCL_${lib}}")
endforeach()
add_library(autoscan_pcl_registration INTERFACE IMPORTED)
target_link_libraries(autoscan_pcl_registration INTERFACE ${AUTOSCAN_PCL_REGISTRATION_LIBRARIES}
                      "${AUTOSCAN_PCL_COMMON_LIBRARY}")
target_include_directories(autoscan_pcl_registration SYSTEM INTERFACE "${AUTOSCAN_PCL_INCLUDE_DIR}")
