# café
joints: café
