NAME          demo
ROWS
 N  cost
 E  c1
COLUMNS
    x  cost  1  c1  1
RHS
    RHS  c1  1e30
ENDATA
