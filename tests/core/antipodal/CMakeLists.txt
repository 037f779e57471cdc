# Tests of core/antipodal.
