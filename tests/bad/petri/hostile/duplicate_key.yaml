places: 1
places: 2
