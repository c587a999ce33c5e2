places: .nan
