# A realistic TclOO program: a bank with accounts, observers, class-wide
# counters, callbacks, sorting by method, exceptions and cleanup.
oo::class create Observable {
    variable observers
    constructor {} { set observers {} }
    method subscribe {cmd} { lappend observers $cmd; return [llength $observers] }
    method Notify {args} {
        foreach cmd $observers { {*}$cmd [self] {*}$args }
    }
}

oo::class create Account {
    superclass Observable
    variable owner balance history
    # a class-wide counter kept in the class object's namespace
    self method count {} {
        my variable created
        if {![info exists created]} { return 0 }
        return $created
    }
    constructor {who {initial 0}} {
        next
        set owner $who
        set balance $initial
        set history [list [list open $initial]]
        namespace upvar [info object namespace [self class]] created created
        incr created
    }
    method owner {} { return $owner }
    method balance {} { return $balance }
    method deposit {amount} {
        if {$amount <= 0} {
            throw {BANK BADAMOUNT} "deposit must be positive, got $amount"
        }
        incr balance $amount
        lappend history [list deposit $amount]
        my Notify deposit $amount
        return $balance
    }
    method withdraw {amount} {
        if {$amount > $balance} {
            return -code error -errorcode [list BANK NOFUNDS $owner] \
                "insufficient funds: $owner has $balance, wants $amount"
        }
        incr balance -$amount
        lappend history [list withdraw $amount]
        my Notify withdraw $amount
        return $balance
    }
    method history {} { return $history }
    method compare {other} {
        expr {[my balance] - [$other balance]}
    }
    destructor {
        puts "closing account of $owner with $balance"
    }
}

oo::class create Savings {
    superclass Account
    variable rate
    constructor {who initial r} {
        next $who $initial
        set rate $r
    }
    method addInterest {} {
        my deposit [expr {int([my balance] * $rate)}]
    }
    method withdraw {amount} {
        if {$amount > 100} {
            throw {BANK LIMIT} "savings withdrawals are limited to 100"
        }
        next $amount
    }
}

# a logging mixin
oo::class create Audited {
    method deposit {amount} {
        puts "audit: [my owner] deposits $amount"
        next $amount
    }
}

set log {}
proc logger {obj event amount} {
    lappend ::log "[$obj owner]:$event:$amount"
}

Account create alice Alice 100
Savings create bob Bob 500 0.1
set carol [Account new Carol 50]
foreach a [list alice bob $carol] { $a subscribe logger }
oo::objdefine alice mixin Audited

alice deposit 25
bob addInterest
$carol withdraw 20
puts [catch {alice withdraw 1000} msg]:$msg
puts $::errorCode
puts [catch {bob withdraw 200} msg]:$msg:$::errorCode
puts [catch {alice deposit -5} msg]:$msg:$::errorCode
try {
    $carol withdraw 500
} trap {BANK NOFUNDS} {msg opts} {
    puts "trapped: $msg ([dict get $opts -errorcode])"
} finally {
    puts "finally ran"
}
puts $log
puts [Account count]
puts [catch {Savings count} msg]:$msg
foreach a [lsort -command {apply {{a b} { $a compare $b }}} [list alice bob $carol]] {
    puts "[$a owner] [$a balance]"
}
puts [alice history]
puts [info object call alice deposit]
puts [lsort [info class instances Account]]
puts [info class instances Savings]

# namespace code callbacks run inside the object
oo::define Account method callback {} { namespace code {my balance} }
set cb [alice callback]
puts [eval $cb]
puts [uplevel #0 $cb]

# a singleton through a metaclass
oo::class create Singleton {
    superclass oo::class
    variable instance
    method create {args} {
        if {![info exists instance]} { set instance [next {*}$args] }
        return $instance
    }
    method new {args} {
        if {![info exists instance]} { set instance [next {*}$args] }
        return $instance
    }
}
Singleton create Config {
    variable settings
    constructor {} { set settings [dict create mode test] }
    method get {key} { dict get $settings $key }
    method set {key value} { dict set settings $key $value }
}
set c1 [Config new]
set c2 [Config new]
puts [expr {$c1 eq $c2}]
$c1 set mode live
puts [$c2 get mode]

# an object deleted in its constructor
oo::class create Stillborn { constructor {} { my destroy } }
puts [catch {Stillborn new} msg]:$msg

# cleanup: destroying the class destroys every account
Account destroy
puts [info commands alice]:[info commands bob]
