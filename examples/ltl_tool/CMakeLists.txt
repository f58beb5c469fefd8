hulk_example(ltl_tool main.cpp)

set(_check "${CMAKE_CURRENT_SOURCE_DIR}/../common/check_run.cmake")
set(_template "F(del & F surv) & (!cap U surv)")
set(_first_mission
  "F(del_1 & F surv_1) & (!cap_1 U surv_1) & F cap_1 & F(del_2 & F surv_2) & (!cap_2 U surv_2) & F cap_2 & F(del_3 & F surv_3) & (!cap_3 U surv_3) & F(del_3 & surv_1)")

# ltl_tool_check(<name> <exit> <stdout regex or ""> <stderr regex or ""> <args...>)
function(ltl_tool_check name exit out err)
  set(_defs -DEXIT=${exit})
  if(NOT out STREQUAL "")
    list(APPEND _defs "-DOUT=${out}")
  endif()
  if(NOT err STREQUAL "")
    list(APPEND _defs "-DERR=${err}")
  endif()
  add_test(NAME example_ltl_tool_${name}
    COMMAND ${CMAKE_COMMAND} ${_defs} -P ${_check} $<TARGET_FILE:ltl_tool> ${ARGN})
  set_tests_properties(example_ltl_tool_${name} PROPERTIES LABELS "example")
endfunction()

ltl_tool_check(accepts_good 0 "^accept\n$" "" accepts "${_template}" "{del} {surv}")
ltl_tool_check(accepts_together 0 "^accept\n$" "" accepts "${_template}" "{del,surv}")
ltl_tool_check(accepts_not_yet 0 "^reject\n$" "" accepts "${_template}" "{del}")
ltl_tool_check(accepts_empty_word 0 "^reject\n$" "" accepts "${_template}" "-")
ltl_tool_check(verdict_good 0 "^good\n$" "" verdict "${_template}" "{} {del} {} {surv}")
ltl_tool_check(verdict_bad 0 "^bad\n$" "" verdict "${_template}" "{cap}")
ltl_tool_check(verdict_inconclusive 0 "^inconclusive\n$" "" verdict "${_template}" "{surv} {cap} {del}")
ltl_tool_check(verdict_valid_on_empty_word 0 "^good\n$" "" verdict "F a | F !a" "-")
ltl_tool_check(verdict_first_mission 0 "^good\n$" ""
  verdict "${_first_mission}" "{del_1} {del_2} {surv_1,del_3} {surv_2} {cap_1,surv_3} {cap_2}")
ltl_tool_check(automaton_hoa 0 "^HOA: v1\nname: .*States: 9\n.*--BODY--\n.*--END--\n$" ""
  automaton "${_template} & F cap" --hoa)
ltl_tool_check(automaton_default_is_hoa 0 "^HOA: v1\n" "" automaton "a U b")
ltl_tool_check(automaton_dot 0 "^digraph automaton [{].*doublecircle" "" automaton "a U b" --dot)
ltl_tool_check(poset_json 0
  "^[{]\"formula\":.*\"status\":\"(optimal|feasible)\",\"parts\":2,\"posets\":[[][{]\"tasks\":[[]\"del_1\",\"surv_1\",\"del_3\""
  "" poset "${_first_mission}" --json)
ltl_tool_check(poset_dot 0 "^digraph poset [{].*rank=same" "" poset "${_first_mission}" --dot)
ltl_tool_check(poset_none 1 "" "no sound poset" poset "a & X b" --dot)
ltl_tool_check(bad_formula 2 "" "^ltl_tool: formula: column 5: expected '.' to close '.' at column 3" verdict "F (a" "-")
ltl_tool_check(not_co_safe 2 "" "^ltl_tool: formula: column 1: 'G' is not syntactically co-safe"
  accepts "G a" "-")
ltl_tool_check(bad_word 2 "" "^ltl_tool: word: column 3: expected ',' or '}'" accepts "F a" "{a")
ltl_tool_check(bad_command 2 "" "^ltl_tool: unknown command 'check'; usage:" check "F a")
ltl_tool_check(missing_word 2 "" "^ltl_tool: accepts takes FORMULA WORD" accepts "F a")
ltl_tool_check(bad_format 2 "" "^ltl_tool: poset takes --json or --dot" poset "F a" --xml)

# Hardening (issue 11): nesting past max_formula_depth is a bad formula (2), a construction
# limit is no answer (1), bytes that are not printable are escaped in messages.
string(REPEAT "(" 1001 _open)
string(REPEAT ")" 1001 _close)
ltl_tool_check(too_deep 2 "" "^ltl_tool: formula: column 1001: the formula nests deeper than max_formula_depth = 1000"
  verdict "${_open}a${_close}" "-")
string(REPEAT "!" 60000 _nots)
ltl_tool_check(too_many_negations 2 "" "max_formula_depth = 1000" accepts "${_nots}a" "-")
# 4200 propositions under one F, in groups of 100 to stay shallow: past max_variables = 4096.
set(_wide "")
foreach(_g RANGE 41)
  set(_group "")
  foreach(_k RANGE 99)
    math(EXPR _p "${_g} * 100 + ${_k}")
    if(_group STREQUAL "")
      set(_group "p${_p}")
    else()
      string(APPEND _group "&p${_p}")
    endif()
  endforeach()
  if(_wide STREQUAL "")
    set(_wide "(${_group})")
  else()
    string(APPEND _wide "&(${_group})")
  endif()
endforeach()
foreach(_command accepts verdict)
  ltl_tool_check(${_command}_limit 1 "" "^ltl_tool: no answer within the limits: part 0 .*max_variables = 4096"
    ${_command} "F(${_wide})" "-")
endforeach()
ltl_tool_check(poset_limit 1 "" "^ltl_tool: no answer within the limits: part 0 .*max_variables = 4096"
  poset "F(${_wide})")
ltl_tool_check(automaton_limit 1 "" "^ltl_tool: no answer within the limits: the formula needs more than max_variables = 4096"
  automaton "F(${_wide})")

# The issue's conjunction of 40 eventualities F p0 & ... & F p39: one state of its monolithic
# automaton has 2^40 transition paths, so the decision-diagram budget stops it (about 2 s and
# 257 MB in Release; the sanitizer stage skips it), while its posets come at once, one
# independent part per eventuality.
set(_forty "F p0")
foreach(_k RANGE 1 39)
  string(APPEND _forty " & F p${_k}")
endforeach()
ltl_tool_check(forty_eventualities_automaton 1 "" "^ltl_tool: no answer within the limits: .*max_bdd_nodes = 4194304"
  automaton "${_forty}")
set_tests_properties(example_ltl_tool_forty_eventualities_automaton PROPERTIES LABELS "example;long_example")
ltl_tool_check(forty_eventualities_poset 0 "p39" "" poset "${_forty}")
string(ASCII 1 _soh)
ltl_tool_check(unprintable_byte 2 "" "^ltl_tool: formula: column 5: unexpected character '.x01'\n$"
  verdict "a & ${_soh}" "-")
ltl_tool_check(unprintable_command 2 "" "^ltl_tool: unknown command 'x.x01'" "x${_soh}" "F a")
