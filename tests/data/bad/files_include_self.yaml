name: self
include: files_include_self.yaml
