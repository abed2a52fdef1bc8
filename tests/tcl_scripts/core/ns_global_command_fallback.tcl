proc gl {} { return global }
namespace eval n { proc test {} { gl } }
puts [n::test]
namespace eval n { proc gl {} { return local } }
puts [n::test]
