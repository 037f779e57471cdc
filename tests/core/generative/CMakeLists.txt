# Tests of core/generative.
