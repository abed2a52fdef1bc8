set env(RQS_T1_TEST) hello
puts [exec sh -c {echo $RQS_T1_TEST}]
unset env(RQS_T1_TEST)
puts "<[exec sh -c {echo $RQS_T1_TEST}]>"
puts [info exists env(PATH)]
