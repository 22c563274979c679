# Tests of layer plant.
