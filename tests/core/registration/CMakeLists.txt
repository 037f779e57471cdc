# Tests of core/registration.
