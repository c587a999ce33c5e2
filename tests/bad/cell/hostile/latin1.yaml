# café
equipment: café
