* milp_solve test input: x + y >= 3 with binary x and y has no solution (exit code 1).
NAME infeasible
ROWS
 N  cost
 G  need
COLUMNS
    MARKER  'MARKER'  'INTORG'
    x  cost  1  need  1
    y  cost  1  need  1
    MARKER  'MARKER'  'INTEND'
RHS
    RHS  need  3
BOUNDS
 UP  BND  x  1
 UP  BND  y  1
ENDATA
