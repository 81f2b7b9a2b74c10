vessel: boat
sensors:
  - {name: gps, plugin: topcon_gps, transport: {type: udp, port: 10110}}
