# HLP_SANITIZE: build every target of this project under the named sanitizers.
#
#   cmake -DHLP_SANITIZE=address,undefined ...
#
# The value is passed to -fsanitize= as given (a comma-separated list understood by GCC and
# Clang, e.g. "address,undefined"). Every sanitizer report aborts the process
# (-fno-sanitize-recover=all), so a test run under it fails on the first report.
# `make sanitize` (tools/run_sanitized.sh) builds the tests this way in a separate build folder.
include_guard(GLOBAL)

set(HLP_SANITIZE "" CACHE STRING
  "Sanitizers for every target, as a -fsanitize= list (e.g. address,undefined); empty: none")
if(HLP_SANITIZE)
  message(STATUS "hybrid_local_planner: building with -fsanitize=${HLP_SANITIZE}")
  add_compile_options(-fsanitize=${HLP_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${HLP_SANITIZE})
endif()
