puts [file exists nope]
file size nope_file_for_error_test
