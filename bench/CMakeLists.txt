# Benchmarks: built with the project, run by hand (see README "Benchmarks").
