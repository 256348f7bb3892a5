option(AUTOSCAN_WERROR "Treat warnings as errors on autoscan targets" OFF)

# Applies the project's warning set to one of our own targets (never to third-party code).
function(autoscan_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           $<$<BOOL:${AUTOSCAN_WERROR}>:-Werror>)
endfunction()
