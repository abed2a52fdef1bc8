# wrong # args of a definition command in the one-command form names it as written
# (a prefix: `oo::define C met`), behind the words before it; in a script, by its name
oo::class create C
foreach s {{oo::define C su -clear x} {oo::define C {su -clear x}} {oo::define C met x} {oo::define C {met x}} {oo::define C superclass -clear x} {oo::define C {superclass -clear x}} {oo::define C var -clear x} {oo::objdefine C var -clear x} {oo::objdefine C {var -clear x}} {oo::define C self var -clear x} {oo::define C {self var -clear x}} {oo::define C expo} {oo::define C {expo}} {oo::define C self} {oo::define C fi -set a b} }  {
  catch $s m; puts "$s -> $m"
}
foreach s {{oo::define C {self met x}} {oo::define C self met x} {oo::define C {se met x}} {oo::define C se var -clear x} {oo::define C {se {var -clear x}}} {oo::define C self {met x}} {oo::define C cons} {oo::define C cons a b c} {oo::define C {cons a b c}} {oo::define C ren a} {oo::define C expo}  {oo::define C unexp}  {oo::define C {unexp}} {oo::define C {des a b}} {oo::define C des a b} {oo::define C cl} {oo::define C cl a b} {oo::define C self cl a b} {oo::objdefine C cl a b} {oo::objdefine C {cl a b}} {oo::objdefine C met a} {oo::define C va} {oo::define C superclass -set}} {
  catch $s m; puts "$s -> $m"
}
