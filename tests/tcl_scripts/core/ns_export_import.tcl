namespace eval lib {
    namespace export pub*
    proc pub1 {} { return one }
    proc pub2 {} { return two }
    proc priv {} { return hidden }
}
namespace import lib::*
puts [pub1] [pub2]
catch {priv} m; puts $m
puts [lsort [namespace eval lib {namespace export}]]
namespace forget lib::pub1
catch {pub1} m; puts $m
puts [pub2]
namespace eval other { namespace import ::lib::pub2; puts [pub2] }
