q0: .nan
