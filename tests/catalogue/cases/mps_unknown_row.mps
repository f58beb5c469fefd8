NAME          demo
ROWS
 N  cost
 L  c1
COLUMNS
    x  cost  1  c2  1
RHS
    RHS  c1  4
ENDATA
