# Script test: cmake --install the build into a scratch prefix; configure, build and run a
# consumer project that finds autoscan with find_package and links every library to run a short
# trial on an installed world; then move the prefix elsewhere and check that the installed
# program still finds its worlds, robots and sensors inside it (not in the source tree).
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(run_checked what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run_checked("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
run_checked("configuring the consumer"
  ${CMAKE_COMMAND} -S "${CONSUMER_SOURCE}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
  "-DCMAKE_PREFIX_PATH=${prefix}"
  # The same instrumentation as the build under test (the asan preset).
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
run_checked("building the consumer" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run_checked("the consumer" "${WORK_DIR}/build/consumer" "${prefix}/share/autoscan/worlds/flat.yaml")
message("${last_output}")
if(NOT last_output MATCHES "wheels: 4" OR NOT last_output MATCHES "trial: [a-z]+ after")
  message(FATAL_ERROR "the consumer did not run a trial: ${last_output}")
endif()

# The installed program, moved with its prefix: its default world (bench physics uses
# worlds/hills.yaml from the data folder) must come from the moved prefix.
set(moved "${WORK_DIR}/moved")
file(RENAME "${prefix}" "${moved}")
run_checked("the moved program"
  "${moved}/bin/autoscan" bench physics --runs 1 --seconds 0.2 --json "${WORK_DIR}/physics.json")
file(READ "${WORK_DIR}/physics.json" report)
string(JSON world GET "${report}" world)
cmake_path(IS_PREFIX moved "${world}" NORMALIZE inside)
if(NOT inside)
  message(FATAL_ERROR "the moved program read ${world}, not its own ${moved}/share/autoscan")
endif()
# A world that names a sensor preset and the default robot resolves both inside the prefix.
run_checked("world check from the moved prefix"
  "${moved}/bin/autoscan" world check "${moved}/share/autoscan/worlds/valley.yaml" --no-spawn)
if(NOT last_output MATCHES "sensor: pandar40p \\(${moved}/share/autoscan/robots/sensors/")
  message(FATAL_ERROR "the sensor preset did not come from the prefix:\n${last_output}")
endif()
message("the moved prefix reads its own data: ${world}")
