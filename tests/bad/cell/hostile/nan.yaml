equipment: .nan
