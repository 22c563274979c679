# Tests of layer integrate.
