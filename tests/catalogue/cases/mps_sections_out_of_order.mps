NAME          demo
COLUMNS
    x  cost  1  c1  1
ROWS
 N  cost
 L  c1
ENDATA
