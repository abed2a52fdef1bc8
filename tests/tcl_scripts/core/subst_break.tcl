puts [subst {a[break]b}]
puts [subst {a[continue]b}]
