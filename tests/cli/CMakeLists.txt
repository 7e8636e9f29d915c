# The command-line parser (flatslide_cli), table-driven.
flatslide_test(cli_test SOURCES cli_test.cc LIBS flatslide_cli)
