x: &k name
*k : 1
