# interp children and aliases list in tclsh's order (its string hash table), unsorted
foreach n {alpha beta gamma delta x y z q1 q2 foo::bar long_name_here a1 b2 c3 d4} {interp create $n}
puts [interp children]
interp create k
foreach n {foo bar baz ::qux l1 l2 zz} {interp alias k $n {} list}
puts [interp aliases k]
