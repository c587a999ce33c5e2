# café
legs: café
