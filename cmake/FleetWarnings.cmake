# fleet_warnings(<target>): the warning set for our own code.
function(fleet_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wno-unused-parameter
                                           -Wno-missing-field-initializers)
endfunction()
