# The shore station of a fleet: `seafuse collect config/example-shore.yaml`
# subscribes to every vessel listed below on the shore link and writes their
# water-quality samples, soundings, tracks and health into one PostgreSQL/PostGIS
# database (docs/fleet.md). Every key is shown, with its default where it has one.

station: lake_shore           # this collector's name (its DDS participant: seafuse/shore/<station>)
log: {level: info}            # debug | info | warn | error
status_period_s: 30           # a line in the log this often: received, written, buffered, given up

database:
  # A libpq connection string (or a postgresql:// URI). Over the network, say how
  # long to wait for a server that does not answer and to notice a dead one:
  #   "host=10.0.0.5 dbname=fleet user=seafuse connect_timeout=5 keepalives_idle=30"
  # Passwords belong in ~/.pgpass (or PGPASSFILE), not here.
  connection: "host=/var/run/postgresql dbname=fleet"
  schema: seafuse             # made, with its tables and PostGIS, when missing
  batch_rows: 1000            # rows per transaction at most
  buffer_rows: 1000000        # rows held while the database is unreachable (about 1 GB);
                              #   beyond, the oldest are given up and counted: load them
                              #   afterwards with `seafuse collect … --backfill survey.gpkg`
  retry_s: 2                  # between attempts to reconnect

dds:                          # the shore link: the same keys as a vessel's link (outputs.dds)
  profile: shore              # no shared memory, 4 participants per peer
  domain: 1                   # the vessels' shore link's domain
  interfaces: [127.0.0.1]     # on the station: the radio network's address
  peers: [127.0.0.1]          # the vessels' addresses, or:
  # discovery_servers:        # a fleet finds itself through a discovery server
  #   - {address: 192.168.1.10, port: 11811, id: 0}
  # security: {…}             # DDS-Security, as on a vessel (docs/subscribing.md)

vessels:                      # each vessel's id (its file's `vessel:`) and topics
  - id: example-boat          # topics default to the vessel file's defaults:
                              #   seafuse/<id>/water_quality, …/soundings, …/state, …/diagnostics
                              #   ('-' in the id becomes '_')
    water_quality: seafuse/example_boat/shore/water_quality   # as the example vessel's shore link names them
    soundings: seafuse/example_boat/shore/soundings
    state: seafuse/example_boat/shore/state                   # the track: decimated states (1 Hz on a shore link)
    diagnostics: seafuse/example_boat/shore/diagnostics       # …/sensors, …/filters and …/outputs under this name
                              # "" for any of these: not collected
  - id: survey-2              # a second boat publishing every topic under the default names
