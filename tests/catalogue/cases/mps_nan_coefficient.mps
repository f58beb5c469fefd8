NAME          demo
ROWS
 N  cost
 L  c1
COLUMNS
    x  cost  nan  c1  1
RHS
    RHS  c1  4
ENDATA
