# drivers: added below
