legs: 1
legs: 2
