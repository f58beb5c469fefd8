NAME          demo
ROWS
 N  cost
 L  c1
COLUMNS
    x  cost  1  c1  1
    x  c1  2
RHS
    RHS  c1  4
ENDATA
