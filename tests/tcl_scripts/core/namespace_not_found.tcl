# the not-found errors of the namespace subcommands (relative and absolute names)
namespace eval a {
catch {namespace parent ::nosuch} m; puts $m
catch {namespace parent nosuch} m; puts $m
catch {namespace upvar ::nosuch x y} m; puts $m
catch {namespace children ::nosuch} m; puts $m
catch {namespace path ::nosuch} m; puts $m
catch {namespace inscope ::nosuch x} m; puts $m
catch {namespace delete ::nosuch} m; puts $m
}
