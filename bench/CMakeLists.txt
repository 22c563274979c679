# filled in by bench work
