# Programs that generate the project's own assets.
