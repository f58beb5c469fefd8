NAME          demo
ROWS
 N  cost
 L  c1
COLUMNS
    x  cost  1  c1  1
RHS
    RHS  c1  4
BOUNDS
 LO BND  x  5
 UP BND  x  3
ENDATA
