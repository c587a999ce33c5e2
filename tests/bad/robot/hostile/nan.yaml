joints: .nan
