option(AUTOSCAN_WERROR "Treat warnings as errors on autoscan targets" OFF)

# Applies the project's warning set and maths options to one of our own targets (never to
# third-party code). The maths options change no result: the code reads neither floating-point
# exception flags nor errno, and without them GCC calls libm for every std::floor of a double
# (the ray walks take several per ray) and checks each std::sqrt for a negative argument.
function(autoscan_set_compile_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           $<$<BOOL:${AUTOSCAN_WERROR}>:-Werror>
                                           -fno-trapping-math -fno-math-errno)
endfunction()

# The headers every file of a target parses, compiled once for it. The command line's files
# each include CLI11 (about 15 s of parsing per file on one core); the libraries' and tests'
# files Eigen, nlohmann::json and GoogleTest.
function(autoscan_precompile target)
  target_precompile_headers(${target} PRIVATE ${ARGN})
endfunction()
