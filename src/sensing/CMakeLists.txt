# Layer sensing: see docs/. Targets are added by this layer's own list.
