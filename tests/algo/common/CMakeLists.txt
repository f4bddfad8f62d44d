# Tests of algo/common are added here.
