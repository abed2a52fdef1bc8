namespace eval util { proc helper {} { return util-helper } }
namespace eval app {
    namespace path ::util
    proc run {} { helper }
}
puts [app::run]
puts [namespace eval app { namespace path }]
