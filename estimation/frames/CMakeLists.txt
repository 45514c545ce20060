# estimation/frames — filled by its module (see estimation/README.md)
