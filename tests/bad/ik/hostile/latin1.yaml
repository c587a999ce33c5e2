# café
poses: café
