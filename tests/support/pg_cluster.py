"""A throwaway PostgreSQL cluster with PostGIS for the fleet collector's tests
and benchmark: made in a temporary folder, listening on a Unix socket only (no
TCP port at all), stopped and removed afterwards.

PostgreSQL refuses to run as root; as root the cluster is run as the `postgres`
user the Debian package makes, and the folder is handed to it.
"""
import glob
import os
import pwd
import shutil
import subprocess
import tempfile


def _bindir():
    try:
        out = subprocess.run(['pg_config', '--bindir'], capture_output=True, text=True, check=True).stdout.strip()
        if os.path.exists(os.path.join(out, 'initdb')):
            return out
    except (OSError, subprocess.CalledProcessError):
        pass
    found = sorted(glob.glob('/usr/lib/postgresql/*/bin/initdb'))
    if not found:
        raise RuntimeError('no PostgreSQL server found (scripts/setup-deps installs postgresql)')
    return os.path.dirname(found[-1])


class PgCluster:
    def __init__(self, database='fleet'):
        self.bindir = _bindir()
        self.root = tempfile.mkdtemp(prefix='seafuse-pg-')
        self.data = os.path.join(self.root, 'data')
        self.socket_dir = os.path.join(self.root, 'sock')
        self.log = os.path.join(self.root, 'server.log')
        os.mkdir(self.socket_dir)
        self.as_user = []
        if os.geteuid() == 0:
            user = pwd.getpwnam('postgres')
            os.chmod(self.root, 0o755)
            for p in (self.root, self.socket_dir):
                os.chown(p, user.pw_uid, user.pw_gid)
            self.as_user = ['runuser', '-u', 'postgres', '--']
        self.user = 'postgres'
        self._run('initdb', '-D', self.data, '--auth=trust', '-U', self.user, '-E', 'UTF8')
        self.database = database
        self.start()
        self.psql(f'CREATE DATABASE {database}', database='postgres')

    def _run(self, tool, *args, check=True):
        return subprocess.run(self.as_user + [os.path.join(self.bindir, tool), *args], capture_output=True,
                              text=True, check=check)

    def conninfo(self, database=None):
        return f'host={self.socket_dir} user={self.user} dbname={database or self.database}'

    def start(self):
        self._run('pg_ctl', '-D', self.data, '-l', self.log, '-w', '-o',
                  f"-k {self.socket_dir} -c listen_addresses=''", 'start')

    def stop(self, mode='fast'):
        """mode 'immediate': as a crash (no checkpoint; the server recovers from its WAL)."""
        self._run('pg_ctl', '-D', self.data, '-m', mode, '-w', 'stop', check=False)

    def psql(self, sql, database=None):
        """Rows of a query, each a list of text fields (tab-separated output)."""
        r = subprocess.run([os.path.join(self.bindir, 'psql'), '-X', '-At', '-F', '\t', '-v', 'ON_ERROR_STOP=1',
                            '-d', self.conninfo(database), '-c', sql], capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f'psql: {sql}: {r.stderr}')
        return [line.split('\t') for line in r.stdout.splitlines() if line]

    def close(self):
        self.stop('immediate')
        shutil.rmtree(self.root, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def main(argv):
    """For tests in other languages: `pg_cluster.py serve` starts a cluster,
    prints its connection string and root folder on one line each, then stops
    it and removes the folder when its standard input closes (the test ended,
    or died); `stop`/`start` lines on standard input stop it as in a crash and
    start it again."""
    import sys
    if argv[1:] != ['serve']:
        sys.exit('usage: pg_cluster.py serve')
    with PgCluster() as pg:
        print(pg.conninfo(), flush=True)
        print(pg.root, flush=True)
        for line in sys.stdin:
            if line.strip() == 'stop':
                pg.stop('immediate')
            elif line.strip() == 'start':
                pg.start()
            print('done', flush=True)


if __name__ == '__main__':
    import sys
    main(sys.argv)
