name: x
include: parts/empty.yaml
