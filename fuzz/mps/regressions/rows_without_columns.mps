* fuzz_mps finding: a model with rows but no columns (the harness took Eigen row()s
* of a matrix without columns, which offsets a null pointer).
NAME empty
ROWS
 N  obj
 L  r1
 L  r2
COLUMNS
RHS
    RHS  r1  1
ENDATA
