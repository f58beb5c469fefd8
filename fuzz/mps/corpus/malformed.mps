* milp_solve test input: line 7 refers to a row that ROWS never declared (exit code 2).
NAME malformed
ROWS
 N  cost
 L  c1
COLUMNS
    x  cost  1  c2  1
RHS
    RHS  c1  1
ENDATA
