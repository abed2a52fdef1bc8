puts stdout ok
puts nosuchchannel text
