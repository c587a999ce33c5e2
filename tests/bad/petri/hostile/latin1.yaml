# café
places: café
