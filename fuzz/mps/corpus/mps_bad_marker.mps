NAME          demo
ROWS
 N  cost
 L  c1
COLUMNS
    M1  'MARKER'  'INTBEGIN'
    x  cost  1  c1  1
RHS
    RHS  c1  4
ENDATA
