# The include rules of the module graph (STYLE.md): dependencies run one way. Each rule names
# a module folder and the modules its headers must not include; a violation fails the test
# with the file and the line.
set(_root "${CMAKE_CURRENT_LIST_DIR}/../include/hulk")
set(_rules
  "core:ltl,task,milp,team,assign,coordinate,sim,fleet,scenario,baseline"
  "ltl:task,milp,team,assign,coordinate,sim,fleet,scenario,baseline"
  "milp:ltl,task,team,assign,coordinate,sim,fleet,scenario,baseline"
  "task:milp,team,assign,coordinate,sim,fleet,scenario,baseline"
  "team:ltl,assign,coordinate,sim,fleet,scenario,baseline"
  "assign:ltl,coordinate,sim,fleet,scenario,baseline"
  "coordinate:team,assign,sim,fleet,scenario,baseline"
  "sim:team,assign,fleet,scenario,baseline"
  "fleet:sim,scenario,baseline"
  # A baseline must not reuse HULK's search or formation (a fair comparison): of assign/ only
  # the vocabulary and the duration estimate that fleet/problem.hpp brings.
  "baseline:team,sim,scenario,assign/plan,assign/search,assign/detail,assign/graph_entries")
set(_bad "")
foreach(_rule ${_rules})
  string(REPLACE ":" ";" _parts "${_rule}")
  list(GET _parts 0 _module)
  list(GET _parts 1 _forbidden)
  string(REPLACE "," ";" _forbidden "${_forbidden}")
  file(GLOB_RECURSE _headers "${_root}/${_module}/*.hpp")
  foreach(_h ${_headers})
    file(STRINGS "${_h}" _lines REGEX "^#include \"hulk/")
    foreach(_line ${_lines})
      foreach(_f ${_forbidden})
        if(_line MATCHES "^#include \"hulk/${_f}[/.]")
          file(RELATIVE_PATH _rel "${_root}/.." "${_h}")
          string(APPEND _bad "${_rel}: ${_line} (${_module} must not include ${_f})\n")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()
if(_bad)
  message(FATAL_ERROR "include rules broken:\n${_bad}")
endif()
message("include rules hold")
