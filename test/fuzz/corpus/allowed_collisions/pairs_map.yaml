pairs: {a: b}
