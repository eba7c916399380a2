bodys:
  - name: box
