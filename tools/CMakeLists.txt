# Host-side programs.
