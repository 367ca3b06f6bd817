class Broken(
    def command(self):
