poses: .nan
