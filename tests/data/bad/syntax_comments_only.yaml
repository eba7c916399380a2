# a scene to be written
# later

