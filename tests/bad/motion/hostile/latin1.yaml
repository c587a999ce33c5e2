# café
points: café
