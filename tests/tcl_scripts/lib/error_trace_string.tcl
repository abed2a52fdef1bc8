proc f {s} { string repeat $s notanumber }
f x
