include: parts
