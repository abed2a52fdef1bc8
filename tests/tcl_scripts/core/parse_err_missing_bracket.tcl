set x [list a b
