namespace eval ns {
    proc helper {} { return ns-helper }
    proc main {} { helper }
}
proc helper {} { return global-helper }
puts [ns::main]
proc ns::other {} { return [helper] }
puts [ns::other]
namespace eval ns { rename helper {} }
puts [ns::main]
