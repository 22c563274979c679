# Tests of layer sensing.
