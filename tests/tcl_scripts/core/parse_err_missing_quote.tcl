puts ok
set x "abc
