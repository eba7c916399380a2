include: parts/nowhere.yaml
