puts x
exit
