switch -regexp -matchvar mv -indexvar iv -- "abc123def" {
    {([a-z]+)([0-9]+)} { puts "$mv | $iv" }
}
switch -regexp -- "xyz" { {^a} { puts a } default { puts "default" } }
catch {switch -matchvar m a {a {}}} e; puts $e
