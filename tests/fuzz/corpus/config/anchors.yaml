a: [1, {b: &x c}, *x]
d: !!str 3
