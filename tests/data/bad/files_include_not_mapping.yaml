include: parts/a_list.yaml
