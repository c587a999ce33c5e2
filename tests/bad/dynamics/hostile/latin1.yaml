# café
q0: café
