legs: .nan
