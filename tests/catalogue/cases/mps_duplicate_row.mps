NAME          demo
ROWS
 N  cost
 L  c1
 G  c1
COLUMNS
    x  cost  1  c1  1
RHS
    RHS  c1  4
ENDATA
