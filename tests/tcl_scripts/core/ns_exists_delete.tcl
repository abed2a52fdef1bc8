namespace eval foo { proc p {} { return fp } }
puts [namespace exists foo] [namespace exists ::foo] [namespace exists bar]
puts [foo::p]
namespace delete foo
puts [namespace exists foo]
catch {foo::p} m; puts $m
catch {namespace delete nosuch} m; puts $m
