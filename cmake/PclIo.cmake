# PCL's point-cloud file I/O (pcl_io, pcl_io_ply, pcl_common) as the target autoscan_pcl_io.
#
# Found by hand rather than with find_package(PCL): Debian's PCLConfig.cmake loads VTK's whole
# CMake package for the io component (a few seconds of every configure, and it fails outright
# in a project without the C language because VTK's MPI target needs it) and hands VTK's
# libraries to every target that links PCL. autoscan needs three PCL libraries and their headers.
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
