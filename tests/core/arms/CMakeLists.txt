# Tests of core/arms.
