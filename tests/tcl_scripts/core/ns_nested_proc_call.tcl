namespace eval outer {
    namespace eval inner { proc f {} { return [namespace current] } }
    proc g {} { inner::f }
}
puts [outer::g]
puts [namespace eval outer {inner::f}]
