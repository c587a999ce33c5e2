points: .nan
