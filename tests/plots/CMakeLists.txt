# The plot scripts' tests (Python unittest, registered with ctest). /usr/bin/python3 is the interpreter with
# matplotlib and numpy (Debian python3-matplotlib, python3-numpy); a bare python3 may be another one.
foreach(_suite test_stats test_figures)
  add_test(NAME plots.${_suite} COMMAND /usr/bin/python3 -m unittest -v ${_suite}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(plots.${_suite} PROPERTIES TIMEOUT 300
                       ENVIRONMENT "MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endforeach()
