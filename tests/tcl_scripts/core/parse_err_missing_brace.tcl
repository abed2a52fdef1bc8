puts before
set x {abc
